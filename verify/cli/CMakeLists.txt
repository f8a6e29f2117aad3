# The `flotilla` host CLI.
add_executable(flotilla flotilla_main.cpp sil_command.cpp campaign_commands.cpp)
target_link_libraries(flotilla PRIVATE flotilla_campaign flotilla_sil flotilla_video flotilla_version
  flotilla_warnings)
add_dependencies(flotilla flotillad)
