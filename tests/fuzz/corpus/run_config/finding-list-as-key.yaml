ldtrack:
? si§š¶c+s: 