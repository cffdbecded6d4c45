"""relcheck.cli"""
