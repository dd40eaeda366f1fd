# ldtrack_motchallenge: the MOTChallenge text formats, read and written in one place (rows of
# gt.txt / results / det.txt, seqinfo.ini, sequence folders, the print precision and the
# distractor class). Sits on common and tracker/core's Box; used by the metrics, the trainers, the
# dataset writer and every command.
ldtrack_add_library(ldtrack_motchallenge
  mot_file.cpp
  seqinfo.cpp
  sequence_folders.cpp
  mot_writer.cpp)
target_link_libraries(ldtrack_motchallenge PUBLIC ldtrack_tracker_core ldtrack_common)
