# Run configuration: bad inputs with their exact error lines, defaults, presets, round trips.
unjam_add_test(config_test
  SOURCES config_errors_test.cpp config_round_trip_test.cpp ensemble_config_test.cpp
          config_limits_test.cpp
  LIBS unjam_config
  LABELS config)
target_compile_definitions(config_test PRIVATE UNJAM_PRESET_DIR="${PROJECT_SOURCE_DIR}/presets")
