"""Drop-in replacements for other information-theory libraries, computed by entrobot's Rust
core: :mod:`entrobot.compat.pyinform` mirrors PyInform (master, v0.2.0-2-g832d8f2 over Inform
1.0.1). The compatibility layers behave exactly like the library they replace, argument orders
and errors included; entrobot's own conventions are those of :mod:`entrobot.info`."""
