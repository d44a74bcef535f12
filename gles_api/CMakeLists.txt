# gles_api: filled in by its owner
