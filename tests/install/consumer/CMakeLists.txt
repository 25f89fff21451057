# A program outside the crackkit tree, as a game's build would have it: it
# finds the installed package and links crackkit::crackkit (tests/install/run.sh).
cmake_minimum_required(VERSION 3.25)
project(crackkit_consumer LANGUAGES CXX)
find_package(crackkit 0.1 REQUIRED)
add_executable(break_mesh main.cpp)
target_link_libraries(break_mesh PRIVATE crackkit::crackkit)
