add_subdirectory(bt)
add_subdirectory(alloc)
add_subdirectory(report)
add_subdirectory(cli)
