# Installing: `cmake --install` into a fresh prefix, and the Debian package from
# cpack unpacked into another, each then used as a user would.
add_test(NAME install.prefix
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install_test.sh prefix ${CMAKE_BINARY_DIR})
add_test(NAME install.deb
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install_test.sh deb ${CMAKE_BINARY_DIR})
set_tests_properties(install.prefix install.deb PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)
# Both read the build's install rules and files: not at the same time as each other.
set_tests_properties(install.prefix install.deb PROPERTIES RESOURCE_LOCK imp_install)
