# Front ends: telltale-cli (always) and telltale (the Qt 6 desktop application).
add_subdirectory(cli)
if(TELLTALE_BUILD_GUI)
  add_subdirectory(gui)
endif()
