add_subdirectory(railvib)
