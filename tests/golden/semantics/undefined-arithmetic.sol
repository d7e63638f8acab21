b t(-a)
