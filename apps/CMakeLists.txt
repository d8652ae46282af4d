# command-line front ends
