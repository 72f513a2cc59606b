# File formats: .npy arrays and .npz archives, belief files with JSON sidecars, PNG pictures,
# and plots drawn with cairo.
add_library(amloc_io
  atomic_file.cc
  directory.cc
  npy.cc
  npz.cc
  belief_sidecar.cc
  belief_io.cc
  sparse_belief_io.cc
  png_image.cc
  cairo_canvas.cc
  figure.cc
  svg_tidy.cc
  colormap.cc
  map_figure.cc
  belief_picture.cc
  plot.cc
)
target_link_libraries(amloc_io
  PUBLIC amloc_common nlohmann_json::nlohmann_json PkgConfig::CAIRO
  PRIVATE PNG::PNG ZLIB::ZLIB PkgConfig::LIBZIP)
