# The aero plugin: the AFTI/F-16 half of the thesis system (gain scheduler, time-varying airframe,
# actuator rate canceller and monitor, flight-condition data file reader).
superblock_add_plugin(superblock_aero NAME aero VERSION 0.1.0
  DESCRIPTION "Aircraft blocks for the Pineiro (1987) AFTI/F-16 system: flight-condition gain scheduler, time-varying state-space airframe, actuator rate canceller (R/CANC) and actuator monitor"
  SOURCES
    flight_data.cpp
    gain_scheduler.cpp
    time_varying_state_space.cpp
    rate_canceller.cpp
    actuator_monitor.cpp
  KERNELS kernels/airframe.hpp kernels/actuator.hpp kernels/schedule.hpp)
superblock_install(superblock_aero DESTINATION ${SUPERBLOCK_PLUGIN_INSTALL_DIR})
target_link_libraries(superblock_aero PRIVATE superblock_lti)
