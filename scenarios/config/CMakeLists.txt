# scenarios/config: YAML configuration reading with file:line:col errors (yaml-cpp).
felis_library(felis_config
  SOURCES
    config_error.cpp
    closest_name.cpp
    scalar_syntax.cpp
    yaml_syntax_error.cpp
    document_state.cpp
    base_file.cpp
    document.cpp
    map_reader.cpp
    overrides.cpp
    text_check.cpp
    file_snapshot.cpp
  DEPS felis_common yaml-cpp)

felis_test(felis_config_test
  SOURCES
    closest_name_test.cpp
    scalar_syntax_test.cpp
    yaml_syntax_error_test.cpp
    base_file_test.cpp
    document_test.cpp
    map_reader_test.cpp
    overrides_test.cpp
    text_check_test.cpp
    file_snapshot_test.cpp
  DEPS felis_config)
