"""(module table follows in a later step)"""
