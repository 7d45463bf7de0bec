# The run and ensemble configurations: TOML via toml++, one schema walked by the parser, the
# checker and the writers. presets/*.toml are embedded as string literals in a generated header
# (re-generated when a preset changes) so a run needs no source tree.
add_library(unjam_config
  config_check.cpp
  config_limits.cpp
  config_paths.cpp
  config_parse.cpp
  config_presets.cpp
  config_text.cpp
  config_write.cpp
  ensemble_config.cpp
  run_config.cpp
)
target_include_directories(unjam_config PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(unjam_config PUBLIC unjam_protocols PkgConfig::TOMLPP fmt::fmt)
foreach(preset paper quick)
  set(preset_file ${PROJECT_SOURCE_DIR}/presets/${preset}.toml)
  file(READ ${preset_file} UNJAM_PRESET_${preset})
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${preset_file})
endforeach()
configure_file(config_presets_data.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/config_presets_data.hpp @ONLY)
target_include_directories(unjam_config PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
