# colcon defaults of this workspace. colcon reads a colcon_defaults.yaml in the folder it runs in
# (colcon-defaults >= 0.2.7), so these apply to colcon run from ros2_ws/ only: build/, install/
# and log/ land here and the packages are found in ../src. bootstrap.sh and test.sh also name
# this file in COLCON_DEFAULTS_FILE for their own colcon runs; setup.bash does not export it, so
# `colcon build` in a user's own (overlay) workspace finds that workspace's packages.
build:
  base-paths: ["../src"]
test:
  base-paths: ["../src"]
  return-code-on-test-failure: true
  event-handlers: ["console_direct-"]
test-result:
  verbose: true
list:
  base-paths: ["../src"]
