# One folder per solver executable; the first (flow) arrives with the finite-volume core issue.
