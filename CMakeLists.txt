cmake_minimum_required(VERSION 3.25)
project(imp VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(IMP_WERROR "Treat warnings as errors" OFF)
add_compile_options(-Wall -Wextra -Wpedantic)
# GCC 12's -O2 vectorises only loops that need no epilogue ("very cheap"), which leaves
# out the loops over a brick's grid points and a mesh's vertices, whose counts are known
# only at run time; the dynamic cost model (-O3's) weighs the epilogue and vectorises
# them. It changes no result: floating-point sums stay in order without -ffast-math.
# Clang has no such option (its vectoriser always weighs the epilogue).
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  add_compile_options(-fvect-cost-model=dynamic)
else()
  # Tests of several conditions without short-circuits, so that loops vectorise, are
  # written with & on purpose.
  add_compile_options(-Wno-bitwise-instead-of-logical)
endif()
if(IMP_WERROR)
  add_compile_options(-Werror)
endif()

# The sanitizer build (scripts/test --sanitize, scripts/fuzz): AddressSanitizer and
# UndefinedBehaviorSanitizer on every target; IMP_FUZZ adds libFuzzer's coverage
# instrumentation and the fuzz targets of fuzz/ (Clang only). See docs/reliability.md.
option(IMP_SANITIZE "Build with -fsanitize=address,undefined" OFF)
option(IMP_FUZZ "Build the libFuzzer targets of fuzz/ (needs Clang and IMP_SANITIZE)" OFF)
if(IMP_FUZZ AND NOT (IMP_SANITIZE AND CMAKE_CXX_COMPILER_ID STREQUAL "Clang"))
  message(FATAL_ERROR "IMP_FUZZ needs IMP_SANITIZE=ON and Clang (CXX=clang++)")
endif()
if(IMP_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
  add_compile_definitions(IMP_SANITIZED=1)
endif()
if(IMP_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

find_package(glm CONFIG REQUIRED)
find_package(fmt CONFIG REQUIRED)
find_package(TinyGLTF CONFIG REQUIRED)
find_package(nlohmann_json CONFIG REQUIRED)
find_package(meshoptimizer CONFIG REQUIRED)
find_package(Eigen3 CONFIG REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
find_package(TBB CONFIG REQUIRED)
find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)
# libedit is linked statically, with the libraries it needs (libtinfo, libbsd, libmd):
# four shared libraries fewer to map and relocate make every run of imp start about
# 1 ms sooner where page faults are dear (a virtual machine). The Debian packages that
# ship the shared libraries ship the archives too. GMP, whose integers decide the
# mesher's exact triangle contacts where doubles leave the sign in doubt, likewise.
# The sanitizer build links the shared libraries: the archives are not instrumented,
# and their allocations would be invisible to LeakSanitizer's stack traces.
# imp_static_archives(target module archive...): the archives in link order, each
# needing those after it.
function(imp_static_archives target module)
  pkg_check_modules(${target}_PKG REQUIRED ${module})
  add_library(${target} INTERFACE)
  target_include_directories(${target} INTERFACE ${${target}_PKG_INCLUDE_DIRS})
  if(IMP_SANITIZE)
    target_link_libraries(${target} INTERFACE ${${target}_PKG_LINK_LIBRARIES})
  else()
    foreach(name ${ARGN})
      find_library(IMP_${name}_ARCHIVE NAMES lib${name}.a REQUIRED)
      target_link_libraries(${target} INTERFACE ${IMP_${name}_ARCHIVE})
    endforeach()
  endif()
endfunction()
imp_static_archives(imp_libedit libedit edit tinfo bsd md)
imp_static_archives(imp_gmp gmpxx gmpxx gmp)
find_package(GTest CONFIG REQUIRED)
find_package(benchmark CONFIG REQUIRED)

include(GNUInstallDirs)

# One library per pipeline stage; each folder's CMakeLists.txt lists its files.
add_subdirectory(src)

# Installed beside the program: the examples, and the web viewer with the three.js
# files scripts/bootstrap copies into it.
install(DIRECTORY examples/ DESTINATION ${CMAKE_INSTALL_DATADIR}/imp/examples)
if(NOT EXISTS ${PROJECT_SOURCE_DIR}/docs/viewer/vendor/three/build/three.module.js)
  message(WARNING "docs/viewer/vendor/three is missing (scripts/bootstrap copies it): the installed viewer would not load")
endif()
install(DIRECTORY docs/viewer/ DESTINATION ${CMAKE_INSTALL_DATADIR}/imp/viewer
        PATTERN package.json EXCLUDE PATTERN README.md EXCLUDE)

# `cpack -G DEB` makes a Debian package; its dependencies are the Debian packages
# of the shared libraries imp links (dpkg-shlibdeps finds them).
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME imp)
set(CPACK_PACKAGE_VENDOR "imp")
set(CPACK_PACKAGE_CONTACT "imp maintainers")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "implicit-modeling language: fields, queries, meshes coloured by curvature")
set(CPACK_PACKAGE_INSTALL_DIRECTORY imp)
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_STRIP_FILES ON)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
include(CPack)

enable_testing()
add_subdirectory(tests)
if(NOT IMP_SANITIZE)   # timings mean nothing under the sanitizers
  add_subdirectory(bench)
endif()
if(IMP_FUZZ)
  add_subdirectory(fuzz)
endif()
