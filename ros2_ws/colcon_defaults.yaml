# colcon defaults for this workspace (ros2_ws/setup.bash exports COLCON_DEFAULTS_FILE to this file).
# Run colcon from ros2_ws/: build/, install/ and log/ land here; the packages live in ../src.
build:
  base-paths: ["../src"]
test:
  base-paths: ["../src"]
  return-code-on-test-failure: true
  event-handlers: ["console_direct-"]
test-result:
  verbose: true
