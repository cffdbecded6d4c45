"""relcheck.smt"""
