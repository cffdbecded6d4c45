"""relcheck.systems"""
