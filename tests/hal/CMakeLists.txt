flotilla_add_test(hal_core_test
  SOURCES
    geodesy_test.cpp
    guided_drive_test.cpp
    holonomic_guidance_test.cpp
    null_platform_test.cpp
    number_text_test.cpp
    pid_test.cpp
    reopening_platform_test.cpp
    surface_guidance_test.cpp
  LIBS flotilla_hal_core)
