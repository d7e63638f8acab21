% GPT-4 form: {T="9:00am"; T="8:00am"}=1 :- slot(T).
{slot("9:00am"); slot("8:00am"); slot("noon")}.
{T="9:00am"; T="8:00am"}=1 :- slot(T).
