# Video: the MP4 with force arrows, rendered on a thread of its own (OSMesa, libav).
add_library(forcesim_video video_overlays.cc video_observer.cc)
add_library(forcesim::video ALIAS forcesim_video)
target_link_libraries(forcesim_video PUBLIC forcesim::observer forcesim::render Threads::Threads
  PRIVATE PkgConfig::LIBAV)
forcesim_export(forcesim_video video)
