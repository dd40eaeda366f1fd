# ByteTrack as the golden palace/expected/bytetrack_mot20.txt was made: the official tracker with
# mot20 True (no score fusion) and no output filter.
bytetrack: {fuse_score: false, min_box_area: 0, max_aspect_ratio: 1000}
