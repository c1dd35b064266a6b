# Example studies live in their folders as TOML files; example programs that
# link the library are built here.
