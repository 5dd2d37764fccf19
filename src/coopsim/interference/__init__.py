"""coopsim.interference"""
