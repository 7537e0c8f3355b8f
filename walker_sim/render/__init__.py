"""Videos of logged full-body runs (optional extra ``video``: imageio and imageio-ffmpeg)."""
