# The `flotilla` host CLI.
add_executable(flotilla flotilla_main.cpp sil_command.cpp campaign_commands.cpp)
target_link_libraries(flotilla PRIVATE flotilla_campaign flotilla_sil flotilla_video flotilla_warnings)
add_dependencies(flotilla flotillad)
target_compile_definitions(flotilla PRIVATE FLOTILLA_VERSION="${PROJECT_VERSION}")
