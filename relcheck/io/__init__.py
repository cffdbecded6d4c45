"""relcheck.io"""
