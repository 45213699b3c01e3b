# A project outside the tree that uses the installed package the way a user would.
cmake_minimum_required(VERSION 3.22)
project(cautery_consumer LANGUAGES CXX)
find_package(cautery ${CAUTERY_VERSION} REQUIRED)
add_executable(consumer main.cc)
target_link_libraries(consumer PRIVATE cautery::core cautery::io)
