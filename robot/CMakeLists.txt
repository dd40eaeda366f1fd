# ldtrack_robot (filled in by its issue)
