# A project that uses an installed windborne as a user's would: find_package and one target.
# Built and run by the ctest Package.ConsumerBuildsAgainstInstallTree (tests/consumer/run_consumer.cmake).
cmake_minimum_required(VERSION 3.18)
project(windborne_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(windborne 0.1 REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE windborne::cfd)
