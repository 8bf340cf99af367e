# The identity of one run, decided once by whoever starts it (the experiment runner, or the
# curiosity node started by hand) and latched on /curiosity/run_info, so that a recorder started
# before or after the run's first turn names and describes the bag the same way.

uint32 MESSAGES_VERSION = 5         # version of curiosity_msgs' interfaces this run was recorded with

std_msgs/Header header              # stamp when the run started
string run_id                       # names the bag folder: <UTC time>_<preset>_s<seed>
string preset                       # experiment preset of the curiosity node
uint64 seed                         # the one seed every random choice of the run flows from
uint32 turns_requested              # the node's 'turns' parameter (extra turns for a resumed run; 0 = until stopped)
string parameters_json              # every parameter of the curiosity node, as a JSON object
string parent_run_id                # the run a resumed run continues ('' for a fresh run)
string parent_path                  # where the parent's bag was found when the run started
uint32 messages_version             # MESSAGES_VERSION of the node that published it
