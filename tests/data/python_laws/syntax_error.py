class Broken:
    def update(self, r, q)
        return 0.0, 0.0
