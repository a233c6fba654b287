# A project outside rfem that uses an installed rfem as its users will (scripts/test-consumer):
#   cmake -S tests/consumer -B B -DCMAKE_PREFIX_PATH=P && cmake --build B && B/rfem_consumer SCENE [END]
cmake_minimum_required(VERSION 3.22)
project(rfem_consumer LANGUAGES CXX)

find_package(rfem 0.1 REQUIRED COMPONENTS studies)

add_executable(rfem_consumer main.cpp)
target_compile_features(rfem_consumer PRIVATE cxx_std_17)
target_link_libraries(rfem_consumer PRIVATE rfem::solver rfem::studies)
