# scenarios/: scenario files and loader, runner, metrics, reports, and the ldtrack CLI.
add_subdirectory(cli)
