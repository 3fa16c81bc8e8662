# stride::files — the file system, in one place: the bounded whole-file read and the atomic file writer
# (temporary file beside the target, fsync, rename); and numbers as text (number_text.hpp). Used by stride::x3d (scene files), stride::world (world
# files) and the CLI; POSIX only (mkstemp, fsync).
add_library(stride_files src/files.cpp src/number_text.cpp)
add_library(stride::files ALIAS stride_files)
set_target_properties(stride_files PROPERTIES EXPORT_NAME files OUTPUT_NAME stride_files)
target_include_directories(stride_files PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(stride_files PUBLIC cxx_std_20)
target_link_libraries(stride_files PUBLIC stride::motion PRIVATE stride_warnings)
install(TARGETS stride_files EXPORT strideTargets)
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
