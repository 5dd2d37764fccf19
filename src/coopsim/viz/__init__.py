"""coopsim.viz"""
