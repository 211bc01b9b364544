add_subdirectory(siglab)
