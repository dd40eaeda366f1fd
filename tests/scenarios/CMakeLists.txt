add_subdirectory(metrics)
add_subdirectory(run)
