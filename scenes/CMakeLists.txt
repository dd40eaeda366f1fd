# ldtrack_scenes (filled in by its issue)
