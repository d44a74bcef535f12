# links: filled in by its owner
