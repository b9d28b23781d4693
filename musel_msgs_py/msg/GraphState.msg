# The managed graph's state (musel_ros.ros.lifecycle_manager), latched on /musel/graph_state and answered by
# /musel/lifecycle_manager/get_graph_state. A graph is active when every node it manages is active.
string UNCONFIGURED=unconfigured   # nothing brought up yet, or taken down by a reset
string COMING_UP=coming up         # a startup or a resume in progress, in bring-up order
string ACTIVE=active               # every managed node is active: the graph serves
string INACTIVE=inactive           # paused: every node configured, none serving
string GOING_DOWN=going down       # a pause, reset or shutdown in progress, in reverse order
string DEGRADED=degraded           # a managed node went away or left its state; the manager brings it back
string FINALIZED=finalized         # shut down: the nodes have ended
string FAILED=failed               # a transition failed; message says which node and why

string state
bool active                        # state == ACTIVE
string[] nodes                     # the managed nodes' full names, in bring-up order
string[] node_states               # each one's lifecycle state label ("unknown": it did not answer)
string message                     # the last change, or the failure
builtin_interfaces/Time stamp
