# host_emu: filled in by its owner
