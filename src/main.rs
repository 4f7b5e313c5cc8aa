fn main() {
    println!("shearbox");
}
