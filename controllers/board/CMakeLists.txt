# What the robot's motor boards do around a control law: the joint torque turned into PWM duty
# through the nominal motor model, the decoupled joint-acceleration input of thesis eq. 5.25, and
# the boards' finite-difference derivative. Nominal parameters only: no MuJoCo, no truth.
add_library(forcesim_board board_derivative.cc joint_torque_to_duty.cc motor_decoupling.cc)
add_library(forcesim::board ALIAS forcesim_board)
forcesim_export(forcesim_board board)
target_link_libraries(forcesim_board PUBLIC forcesim::actuation forcesim::estimator Eigen3::Eigen)
