# cmake -DFILE=<installed binary> -DDEBUG_DIR=<folder> -DOBJCOPY=<objcopy> -DSTRIP=<strip> -P split_debug.cmake
# Moves the debug information of FILE to DEBUG_DIR/<name>.debug and strips FILE; a shared object or
# executable gets a .gnu_debuglink to it (gdb looks in <its folder>/.debug/).
get_filename_component(name "${FILE}" NAME)
file(MAKE_DIRECTORY "${DEBUG_DIR}")
execute_process(COMMAND "${OBJCOPY}" --only-keep-debug "${FILE}" "${DEBUG_DIR}/${name}.debug" COMMAND_ERROR_IS_FATAL ANY)
execute_process(COMMAND "${STRIP}" --strip-debug "${FILE}" COMMAND_ERROR_IS_FATAL ANY)
if(NOT name MATCHES "\\.a$")
  execute_process(COMMAND "${OBJCOPY}" "--add-gnu-debuglink=${DEBUG_DIR}/${name}.debug" "${FILE}" COMMAND_ERROR_IS_FATAL ANY)
endif()
