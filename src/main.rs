fn main() {
    println!("gimbal: the tutor is not built yet");
}
