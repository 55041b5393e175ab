# ppconv_regress: `ppconv regress`, the co-simulation regression as a command (README "The
# regression"): a matrix (TOML) expanded into runs, each a `ppconv render` or `ppconv table` child
# process, run locally or as a Slurm job array, and summarised (table, JUnit XML, JSON). It uses
# the front end (scenes, the estimate) and nothing uses it but the ppconv command line.
add_library(ppconv_regress STATIC matrix.cpp runner.cpp plan.cpp collect.cpp slurm.cpp command.cpp)
target_include_directories(ppconv_regress PUBLIC ${PROJECT_SOURCE_DIR}/testbench)
target_compile_options(ppconv_regress PRIVATE ${PPCONV_WARNINGS})
target_link_libraries(ppconv_regress PUBLIC ppconv_frontend CLI11::CLI11 nlohmann_json::nlohmann_json PkgConfig::TOMLPP)
