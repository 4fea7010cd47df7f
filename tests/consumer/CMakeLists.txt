# A project outside the tree that uses the installed package: find_package(tremor), link
# tremor::response, compute one G(jw). Built and run by the CTest case "installed package".
cmake_minimum_required(VERSION 3.25)
project(tremor_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(tremor CONFIG REQUIRED)
add_executable(consumer consumer.cpp)
target_link_libraries(consumer PRIVATE tremor::response)
