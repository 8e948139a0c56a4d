# Builds against the installed package through find_package(oxvdb): the shared and
# the static imported targets.
cmake_minimum_required(VERSION 3.16)
project(oxvdb_cmake_test C)
find_package(oxvdb 0.1 REQUIRED)
add_executable(smoke_cmake_shared ../smoke.c)
target_link_libraries(smoke_cmake_shared PRIVATE oxvdb::oxvdb)
add_executable(smoke_cmake_static ../smoke.c)
target_link_libraries(smoke_cmake_static PRIVATE oxvdb::oxvdb_static)
