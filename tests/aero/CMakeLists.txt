superblock_add_test(test_aero
  SOURCES aero_fixture.cpp test_flight_data.cpp test_gain_scheduler.cpp test_actuator.cpp
          test_airframe.cpp test_sensors.cpp test_step_loop.cpp test_accelerate.cpp
          test_kernels.cpp ${SUPERBLOCK_TEST_SUPPORT}/alloc_counter.cpp
  LIBS superblock_lti
  PLUGINS superblock_std superblock_aero)
target_include_directories(test_aero PRIVATE ${PROJECT_SOURCE_DIR}/plugins/aero)  # its kernels
