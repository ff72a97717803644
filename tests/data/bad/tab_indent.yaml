name: bad
	duration: 5.0
