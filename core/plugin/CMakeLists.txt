# The host's side of the plugin ABI: Boost.DLL loading, version checks, RAII instance handles.
add_library(siglab_plugin STATIC library.cpp registry.cpp instances.cpp sha256.cpp)
# Its own include root only: <siglab/plugin/xxx.hpp>. Not installed: no plugin loads plugins.
target_include_directories(siglab_plugin PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
# BOOST_DLL_USE_STD_FS: Boost.DLL on std::filesystem; Boost::filesystem stays linked for safety.
target_link_libraries(siglab_plugin PUBLIC siglab_abi siglab_sdk PRIVATE Boost::headers Boost::filesystem ${CMAKE_DL_LIBS})
