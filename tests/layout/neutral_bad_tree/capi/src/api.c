/* Comments in capi/src may say cm: only the public headers are documentation. */
const char *kUnit = "V";
