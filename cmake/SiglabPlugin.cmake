# siglab_add_plugin(<target> SOURCES <files...> [LINK <libs...>] [OUTPUT_DIRECTORY <dir>])
#
# Declares a plugin library the siglab host can load: a MODULE built with hidden visibility, a
# version script that exports only siglab_plugin_entry, and -z defs so a missing symbol fails at
# link time rather than at load time. Used in-tree and, installed, by out-of-tree plugins.
set(SIGLAB_PLUGIN_MAP "${CMAKE_CURRENT_LIST_DIR}/siglab_plugin.map")

function(siglab_add_plugin target)
  cmake_parse_arguments(P "" "OUTPUT_DIRECTORY" "SOURCES;LINK" ${ARGN})
  if(NOT P_SOURCES)
    message(FATAL_ERROR "siglab_add_plugin(${target}): SOURCES is required")
  endif()
  add_library(${target} MODULE ${P_SOURCES})
  target_link_libraries(${target} PRIVATE siglab::sdk ${P_LINK})
  set_target_properties(${target} PROPERTIES
    PREFIX ""
    C_VISIBILITY_PRESET hidden
    CXX_VISIBILITY_PRESET hidden
    VISIBILITY_INLINES_HIDDEN ON
    LINK_DEPENDS "${SIGLAB_PLUGIN_MAP}")
  target_link_options(${target} PRIVATE "LINKER:--version-script=${SIGLAB_PLUGIN_MAP}" "LINKER:-z,defs")
  if(P_OUTPUT_DIRECTORY)
    set_target_properties(${target} PROPERTIES LIBRARY_OUTPUT_DIRECTORY "${P_OUTPUT_DIRECTORY}")
  elseif(DEFINED SIGLAB_PLUGIN_OUTPUT_DIR)
    # In the siglab tree: a built-in plugin, beside the host in the build and in the install.
    set_target_properties(${target} PROPERTIES LIBRARY_OUTPUT_DIRECTORY "${SIGLAB_PLUGIN_OUTPUT_DIR}")
    install(TARGETS ${target} LIBRARY DESTINATION ${SIGLAB_PLUGIN_SUBDIR})
  endif()
endfunction()
