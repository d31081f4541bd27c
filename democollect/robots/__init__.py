"""Robot backends (arm, gripper, hand) behind small protocols; see base.py."""
