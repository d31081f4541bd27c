"""Cameras, AprilTag detection and the object tracker."""
