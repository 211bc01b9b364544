# Benchmark programs: they print figures; nothing here asserts on time.
foreach(dir nn algorithms envs db sig mbpo sweep run)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
