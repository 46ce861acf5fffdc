cmake_minimum_required(VERSION 3.25)
project(towtank VERSION 0.1.0 LANGUAGES C CXX)

# towtank: a numerical towing tank (CFDShip-Iowa v4 style) — see README.md and docs/.

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type: Release, Debug, RelWithDebInfo" FORCE)
endif()

option(TOWTANK_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(TOWTANK_WERROR "Treat compiler warnings as errors" OFF)
option(TOWTANK_BUILD_TESTS "Build the Catch2 unit tests" ON)

add_library(towtank_warnings INTERFACE)
target_compile_options(towtank_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
                       -Wno-sign-conversion $<$<BOOL:${TOWTANK_WERROR}>:-Werror>)
if(TOWTANK_SANITIZE)
  target_compile_options(towtank_warnings INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer)
  target_link_options(towtank_warnings INTERFACE -fsanitize=address,undefined)
endif()

include(cmake/Dependencies.cmake)

add_subdirectory(shared)
add_subdirectory(solver)
add_subdirectory(protocol)
add_subdirectory(suggar_like)

if(TOWTANK_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
