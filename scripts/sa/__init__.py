"""Parts of the speed-accuracy study (scripts/speed_accuracy.py)."""
