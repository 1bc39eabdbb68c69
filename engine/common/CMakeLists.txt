# engine/common: small std-only utilities shared by the engine layers.
felis_library(felis_common SOURCES atomic_file.cpp csv.cpp number_text.cpp temporary_files.cpp)

felis_test(felis_common_test SOURCES atomic_file_test.cpp csv_test.cpp number_text_test.cpp DEPS felis_common)
