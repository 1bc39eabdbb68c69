# engine/common: small std-only utilities shared by the engine layers.
felis_library(felis_common SOURCES atomic_file.cpp)
