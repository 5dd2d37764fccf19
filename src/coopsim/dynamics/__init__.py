"""coopsim.dynamics"""
