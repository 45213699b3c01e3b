# sim: the cautery simulator. PLACEHOLDER (app/ needs register_sim_command); the sim engineer
# replaces it with the real library.
find_package(CLI11 CONFIG REQUIRED)
add_library(cautery_sim sim_command.cc)
add_library(cautery::sim ALIAS cautery_sim)
target_include_directories(cautery_sim PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
target_link_libraries(cautery_sim PUBLIC cautery::core CLI11::CLI11)
target_compile_features(cautery_sim PUBLIC cxx_std_20)
