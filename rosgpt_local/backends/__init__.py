"""Model backends (one file each). Only transformers today; importing this package is cheap."""
