"""coopsim.trajectory"""
