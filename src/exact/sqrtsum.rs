pub struct SqrtSum;
