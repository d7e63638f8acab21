% Exactly two of three.
{x; y; z} = 2.
