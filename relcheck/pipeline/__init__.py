"""relcheck.pipeline"""
