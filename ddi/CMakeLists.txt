# ddi: filled in by its owner
