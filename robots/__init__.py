"""Robot descriptions (MJCF) written for this project; their metadata lives in conf/robot/."""
