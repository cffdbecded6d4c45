"""relcheck.encode"""
