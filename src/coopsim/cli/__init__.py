"""coopsim.cli"""
