# Model-error sensitivity (issue "Fidelity", no iCub tool reports it): the estimator's URDF with
# every link's mass (and inertia) by -10 % and +10 %, one link per run, on the fast free motion (../free_motion_fast.yaml) with ideal sensors
# and exact derivatives, so that the F/T prediction error is the model error alone. sweep.csv
# has, per run, the prediction mean and sigma per limb and axis (estimator.<sensor>.prediction_*).
#   build/scenarios/icub_forcesim_run sweep scenarios/sweeps/model_error_mass.yaml | parallel -j2
#   build/scenarios/icub_forcesim_run collect scenarios/sweeps/model_error_mass.yaml
name: model_error_mass
scenario: ../free_motion_fast.yaml
output: runs/model_error_mass
set:
  duration: 4.5
  noise: ideal
  estimator.derivatives: exact
  estimator.period: 0.001
  estimator.ft_offset_calibration: false
grid:
  - {field: estimator.mass_scale, per_link: [0.9, 1.1]}
flags: [--no-video, --no-csv]
