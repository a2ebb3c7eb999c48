// checks of a job against its compiled scene (helper A fills this in)
