# Plugins that exist only to exercise the host's error paths.
set(RAILVIB_PLUGIN_OUTPUT_DIR ${CMAKE_CURRENT_BINARY_DIR})
railvib_add_plugin(test_plugin_wrong_abi NAME wrong-abi SOURCES wrong_abi.cpp NO_INSTALL)
railvib_add_plugin(test_plugin_throws NAME throws SOURCES throws.cpp NO_INSTALL)
railvib_add_plugin(test_plugin_unnamed NAME not-a-plugin SOURCES not_a_plugin.cpp NO_INSTALL)
railvib_add_plugin(test_plugin_mislabelled NAME mislabelled SOURCES mislabelled.cpp NO_INSTALL)
railvib_add_plugin(test_plugin_misnamed NAME misnamed SOURCES misnamed.cpp NO_INSTALL)
railvib_add_plugin(test_plugin_null_object NAME null-object SOURCES null_object.cpp NO_INSTALL)
add_custom_target(railvib_test_plugins DEPENDS test_plugin_wrong_abi test_plugin_throws
  test_plugin_unnamed test_plugin_mislabelled test_plugin_misnamed test_plugin_null_object)
