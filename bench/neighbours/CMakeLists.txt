# benchmark: neighbour lists
