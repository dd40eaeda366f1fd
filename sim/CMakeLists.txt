# ldtrack_sim (filled in by its issue)
