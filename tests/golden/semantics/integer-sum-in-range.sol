r s
