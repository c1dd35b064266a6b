# The plugin SDK: public headers (include/railvib/plugin), the CMake helper
# (cmake/RailvibPlugin.cmake) and a template plugin that builds out of tree
# (template-foundation/, built by a test against an installed railvib).
