# A project outside the crass tree that uses the installed package, exactly as a
# user's program would.
cmake_minimum_required(VERSION 3.16)
project(crass_consumer LANGUAGES CXX)
find_package(crass REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE crass::filters)
