variables:
	x: int
