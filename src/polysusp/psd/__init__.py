"""polysusp.psd"""
