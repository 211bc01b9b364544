# siglab_embed_text(<target> <symbol> <file>)
# Compiles <file>'s text into <target> as `extern const char* const <symbol>` (namespace siglab),
# so the installed host needs no data files. Reconfigures when the file changes.
function(siglab_embed_text target symbol file)
  get_filename_component(abs "${file}" ABSOLUTE)
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${abs}")
  file(READ "${abs}" SIGLAB_EMBED_TEXT)
  set(SIGLAB_EMBED_SYMBOL "${symbol}")
  set(out "${CMAKE_CURRENT_BINARY_DIR}/embedded_${symbol}.cpp")
  configure_file("${PROJECT_SOURCE_DIR}/cmake/embedded_text.cpp.in" "${out}" @ONLY)
  target_sources(${target} PRIVATE "${out}")
endfunction()
