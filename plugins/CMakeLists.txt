# The plugin SDK: public headers (include/railvib/plugin), the CMake helper
# (cmake/RailvibPlugin.cmake) and template plugins that build out of tree
# (template-foundation/, template-integrator/; built by a test against an
# installed railvib).
