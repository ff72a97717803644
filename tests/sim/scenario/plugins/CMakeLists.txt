# Controller plugins the plugin tests load: built as a user builds one (a MODULE linked
# against wmrsim::controller_plugin, here the in-tree header), among them broken ones.
# wmr_add_test_plugin(NAME SOURCE): lib<NAME>.so in this folder's build directory.
function(wmr_add_test_plugin name source)
  add_library(${name} MODULE ${source})
  target_link_libraries(${name} PRIVATE wmrsim::controller_plugin wmrsim_warnings)
  # As a user's plugin would be built: only the entry symbol is exported.
  set_target_properties(${name} PROPERTIES CXX_VISIBILITY_PRESET hidden
    VISIBILITY_INLINES_HIDDEN ON)
endfunction()

# Kanayama's law, written against the SDK alone: must reproduce the built-in exactly
# (std::numbers::pi for the angle wrap, as controller/angle.h; the others build as C++17,
# the SDK's minimum).
wmr_add_test_plugin(kanayama_plugin kanayama_plugin.cc)
target_compile_features(kanayama_plugin PRIVATE cxx_std_20)
# update() throws on a chosen call, a std::exception or not.
wmr_add_test_plugin(throwing_plugin throwing_plugin.cc)
# A law without WMRSIM_CONTROLLER_PLUGIN: no entry symbol.
wmr_add_test_plugin(no_entry_plugin no_entry_plugin.cc)
# Built as if against a header of another plugin ABI.
wmr_add_test_plugin(wrong_abi_plugin wrong_abi_plugin.cc)

# wmr_use_test_plugins(TARGET): builds the plugins before TARGET and gives it each one's
# path as WMRSIM_TEST_PLUGIN_<name>.
function(wmr_use_test_plugins target)
  foreach(plugin kanayama_plugin throwing_plugin no_entry_plugin wrong_abi_plugin)
    add_dependencies(${target} ${plugin})
    target_compile_definitions(${target} PRIVATE
      WMRSIM_TEST_PLUGIN_${plugin}="$<TARGET_FILE:${plugin}>")
  endforeach()
endfunction()
