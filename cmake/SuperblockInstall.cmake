# superblock_install(<target> DESTINATION <dir> [EXPORT <set>]): installs the target stripped; its
# debug information goes to the build's debug-info/ folder, installed beside it in <dir>/.debug/ by
# the `debug` component only (cmake --install <build> --component debug), so the default prefix holds
# no debug information. docs/reliability.md: install sizes.
function(superblock_install target)
  cmake_parse_arguments(ARG "" "DESTINATION;EXPORT" "" ${ARGN})
  if(ARG_EXPORT)
    install(TARGETS ${target} EXPORT ${ARG_EXPORT} DESTINATION ${ARG_DESTINATION})
  else()
    install(TARGETS ${target} DESTINATION ${ARG_DESTINATION})
  endif()
  if(NOT CMAKE_OBJCOPY OR NOT CMAKE_STRIP)
    return()
  endif()
  set(debug_dir "${PROJECT_BINARY_DIR}/debug-info/${ARG_DESTINATION}")
  install(CODE "execute_process(COMMAND \"${CMAKE_COMMAND}\"
    \"-DFILE=\$ENV{DESTDIR}\${CMAKE_INSTALL_PREFIX}/${ARG_DESTINATION}/$<TARGET_FILE_NAME:${target}>\"
    \"-DDEBUG_DIR=${debug_dir}\" \"-DOBJCOPY=${CMAKE_OBJCOPY}\" \"-DSTRIP=${CMAKE_STRIP}\"
    -P \"${PROJECT_SOURCE_DIR}/cmake/split_debug.cmake\" COMMAND_ERROR_IS_FATAL ANY)")
  install(FILES "${debug_dir}/$<TARGET_FILE_NAME:${target}>.debug" DESTINATION "${ARG_DESTINATION}/.debug"
    COMPONENT debug EXCLUDE_FROM_ALL OPTIONAL)
endfunction()
