p q r
