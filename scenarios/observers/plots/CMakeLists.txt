# Plots: gnuplot scripts with their decimated data, drawn in the background (gnuplot_jobs.h).
add_library(forcesim_plots gnuplot_jobs.cc plot_decimation.cc run_plots.cc plot_observer.cc)
add_library(forcesim::plots ALIAS forcesim_plots)
target_link_libraries(forcesim_plots PUBLIC forcesim::grading forcesim::recording)
forcesim_export(forcesim_plots plots)
