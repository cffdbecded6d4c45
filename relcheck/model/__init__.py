"""relcheck.model"""
