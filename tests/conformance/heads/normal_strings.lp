% Strings compared in a head.
{t("9:00am"); t("8:00am")}.
T="9:00am" :- t(T).
