<?xml version="1.0"?>
<!-- Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0 -->
<!--
  One experiment run on the simulator: the five nodes of `ros2 run curiosity_bringup experiment`,
  with the parameters curiosity_bringup.experiment_plan.commands() gives them for a preset.

    ros2 launch curiosity_bringup experiment.launch.xml preset:=experiment2 seed:=3 turns:=300

  The run ends when the curiosity node exits after its turns (on_exit="shutdown"); every other
  node then gets SIGINT, and the recorder closes the bag in <out>/<run-id>/. Unlike the runner,
  this file writes no report (ros2 run curiosity_report report BAG does) and does not pick a
  free ROS_DOMAIN_ID: it runs on the shell's. docs/launch.md has more.
  Standard launch XML: it runs the same under a real ROS 2 `ros2 launch`.
-->
<launch>
  <arg name="preset" default="experiment2" description="the experiment preset">
    <choice value="baseline"/>
    <choice value="experiment1"/>
    <choice value="experiment2"/>
    <choice value="experiment3"/>
    <choice value="experiment2_grounding"/>
  </arg>
  <arg name="seed" default="0" description="the seed of the run (every node's)"/>
  <arg name="turns" default="300" description="turns of the run"/>
  <arg name="layout" default=""
       description="the arena: a layout YAML file (a value with a '/' or a '.'), or the name of a shipped one (close_pair, ...); '' = the paper's arena"/>
  <arg name="out" default="bags" description="folder of the run bags (the recorder's bag_root)"/>
  <arg name="run_id" default="" description="the run's id, which names its bag; '' = the curiosity node's: UTC time_preset_sSEED"/>
  <arg name="embedder" default="" description="perception embedder instead of the preset's (e.g. presence); '' = the preset's"/>
  <arg name="clip_model" default="" description="CLIP checkpoint folder (experiment1, 2); '' = none: efficientnet instead"/>
  <arg name="yolo_cfg" default="" description="YOLO darknet .cfg; with yolo_weights the detector of every preset but experiment3"/>
  <arg name="yolo_weights" default="" description="YOLO darknet .weights"/>
  <arg name="sam_checkpoint" default="" description="SAM .pth checkpoint (experiment3); '' = the threshold detector"/>
  <arg name="dinov2_model" default="" description="DINOv2 checkpoint folder (experiment3); '' = efficientnet"/>
  <arg name="start_perception" default="true" description="start our perception node; false: your own serves /perception/perceive (docs/extending.md)"/>
  <arg name="start_wac" default="true" description="start our wac node; false: your own grounding node, or none"/>

  <!-- experiment_plan.perception_for: the preset's back-ends where their checkpoints are given,
       the threshold detector and efficientnet embedder where not (baseline: presence). -->
  <let name="perception_detector"
       value="$(eval &quot;'sam' if '$(var preset)' == 'experiment3' and '$(var sam_checkpoint)' else 'yolo' if '$(var preset)' != 'experiment3' and '$(var yolo_cfg)' and '$(var yolo_weights)' else 'threshold'&quot;)"/>
  <let name="perception_embedder"
       value="$(eval &quot;'$(var embedder)' or ('presence' if '$(var preset)' == 'baseline' else 'clip' if '$(var preset)' != 'experiment3' and '$(var clip_model)' else 'dinov2' if '$(var preset)' == 'experiment3' and '$(var dinov2_model)' else 'efficientnet')&quot;)"/>
  <!-- experiment_plan.resolve_layout: a file, or the name of an arena in cozmo_bridge/config. -->
  <let name="layout_file"
       value="$(eval &quot;'$(var layout)' if not '$(var layout)' or '/' in '$(var layout)' or '.' in '$(var layout)' else '$(find-pkg-share cozmo_bridge)/config/$(var layout).yaml'&quot;)"/>

  <!-- The recorder drains what is still coming for up to 5 s at a stop, then closes the bag. -->
  <node pkg="curiosity_bag" exec="recorder" name="recorder" output="screen" sigterm_timeout="10">
    <param name="bag_root" value="$(var out)"/>
  </node>
  <node pkg="grounding" exec="wac" name="wac" output="screen" if="$(var start_wac)">
    <param from="$(find-pkg-share curiosity_bringup)/config/$(var preset).yaml"/>
    <param name="seed" value="$(var seed)"/>
  </node>
  <!-- Nothing reads the camera stream during a run (each turn's frame comes in the motion's
       result): camera_rate_hz 0, as the runner sets it. -->
  <node pkg="cozmo_bridge" exec="bridge" name="bridge" output="screen">
    <param name="backend" value="sim"/>
    <param name="seed" value="$(var seed)"/>
    <param name="layout_file" value="$(var layout_file)"/>
    <param name="camera_rate_hz" value="0.0"/>
  </node>
  <node pkg="perception" exec="perception" name="perception" output="screen"
        if="$(var start_perception)">
    <param from="$(find-pkg-share curiosity_bringup)/config/$(var preset).yaml"/>
    <param name="detector" value="$(var perception_detector)"/>
    <param name="embedder" value="$(var perception_embedder)"/>
    <param name="yolo_cfg" value="$(var yolo_cfg)"/>
    <param name="yolo_weights" value="$(var yolo_weights)"/>
    <param name="clip_model" value="$(var clip_model)"/>
    <param name="sam_checkpoint" value="$(var sam_checkpoint)"/>
    <param name="dinov2_model" value="$(var dinov2_model)"/>
  </node>
  <!-- The curiosity node exits after its turns, and that ends the launch. -->
  <node pkg="curiosity" exec="curiosity" name="curiosity" output="screen" on_exit="shutdown"
        sigterm_timeout="15">
    <param from="$(find-pkg-share curiosity)/config/$(var preset).yaml"/>
    <param name="seed" value="$(var seed)"/>
    <param name="turns" value="$(var turns)"/>
    <param name="run_id" value="$(var run_id)"/>
    <!-- Every node starts at once: the first turn waits for the recorder and wac to listen. -->
    <param name="wait_for_turn_subscribers" value="$(eval &quot;2 if '$(var start_wac)' == 'true' else 1&quot;)"/>
  </node>
</launch>
