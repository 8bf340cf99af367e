# The two commands of the README. Both bootstrap first (seconds when nothing changed).
.PHONY: demo test bootstrap clean

demo: bootstrap
	@bash ros2_ws/demo.sh

test: bootstrap
	@bash ros2_ws/test.sh

bootstrap:
	@bash ros2_ws/bootstrap.sh

# Removes the workspace outputs (not .venv: reinstalling it takes minutes).
clean:
	rm -rf ros2_ws/build ros2_ws/install ros2_ws/log ros2_ws/.stamp-build test-results
