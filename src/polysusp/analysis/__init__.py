"""polysusp.analysis"""
