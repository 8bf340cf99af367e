# Ours, not the paper's: experiment 2's exploration (cosine competence, variance-of-cosine split,
# the same tree and run parameters), run by the experiment runner with the perception and WAC
# options that ground words better (curiosity_bringup.experiment_plan says which).
# Keyed /** so that the replay node (/curiosity_replay) takes the same file.
/**:
  ros__parameters:
    preset: experiment2_grounding
