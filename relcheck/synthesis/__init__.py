"""relcheck.synthesis"""
