# Pictures of a simulated scene: the off-screen renderer (OSMesa), the MP4 writer (libav) and
# the PNG writer (libpng). Only what draws links this; physics alone is forcesim::sim.
add_library(forcesim_render offscreen_renderer.cc video_writer.cc png_writer.cc)
add_library(forcesim::render ALIAS forcesim_render)
forcesim_export(forcesim_render render)
target_link_libraries(forcesim_render PUBLIC forcesim::sim PRIVATE PkgConfig::OSMESA PkgConfig::LIBAV PkgConfig::PNG)
