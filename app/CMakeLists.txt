# Thin: CLI sub-commands, session state machine, protocol.
