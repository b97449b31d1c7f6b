sample_time: [0.001]
encoders: {ticks_per_revolution: 1e400, sigma: -1}
imu: {angular_acceleration: yes, gyro_sigma: {a: 1}}
estimator: {velocity_window: 99999999999, period: 0, ft_offset_calibration_samples: -3}
