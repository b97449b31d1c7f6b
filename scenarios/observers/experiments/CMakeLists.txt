# The thesis' experiments as observers: control, stiffness (Boost.Math's Student's t for the fits'
# confidence intervals), the external F/T sensor, contact detection, limb contacts.
add_library(forcesim_experiment_observers control_observer.cc stiffness_observer.cc external_ft_observer.cc
  contact_detection_observer.cc limb_contact_observer.cc line_fit.cc)
add_library(forcesim::experiment_observers ALIAS forcesim_experiment_observers)
target_link_libraries(forcesim_experiment_observers PUBLIC forcesim::grading forcesim::recording forcesim::plots
  PRIVATE Boost::headers)
forcesim_export(forcesim_experiment_observers experiment_observers)
