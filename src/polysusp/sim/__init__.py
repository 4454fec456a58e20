"""polysusp.sim"""
