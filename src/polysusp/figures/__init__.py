"""polysusp.figures"""
