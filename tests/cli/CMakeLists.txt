# Examples run as tests through the real binary (added with the CLI).
